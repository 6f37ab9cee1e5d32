# expect: (document)
- name: a list at the top level
