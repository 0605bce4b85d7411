controller: &a {type: fstsmc, m: 3}
observer: *a
