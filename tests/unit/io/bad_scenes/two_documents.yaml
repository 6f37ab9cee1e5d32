# expect: (document)
name: first
---
name: second
