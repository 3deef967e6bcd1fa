%YAML:1.0
---sifier: mlp
s:
   - cone
   - sphe :hiÿight7A294ze$02
