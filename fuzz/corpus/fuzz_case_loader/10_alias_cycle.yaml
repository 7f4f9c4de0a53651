a: &x [1, 2, *x]
b: &y {k: *y}
