a: &x {length_m: 20}
hose: *x
? [k]
: 1
