%YAML:1.0
---

   - ne
-   - 
- 0ehël[ á0
 oc    ls: 51
  rowé: 1
 cols: 1