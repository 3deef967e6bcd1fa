%YAML:1.0
---
   - nsh
- 0
   - sh
- 0eh‘1