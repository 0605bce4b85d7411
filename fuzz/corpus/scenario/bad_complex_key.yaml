? [name]
: x
