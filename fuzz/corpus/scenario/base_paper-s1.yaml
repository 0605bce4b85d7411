base: paper-s1
name: paper-s1-copy
