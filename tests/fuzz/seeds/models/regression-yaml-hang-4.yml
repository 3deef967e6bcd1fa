%YAML:1.0
---
     cols: 91
-­

-
     cols: 91
-­

     cols:58
