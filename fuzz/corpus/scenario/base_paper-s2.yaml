base: paper-s2
name: paper-s2-copy
