# expect: (document)
