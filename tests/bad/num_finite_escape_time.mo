// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 2 --interval 0.1
// exit: 2
// code: E303
// at: none
// csv: $OUT/r.csv
// csv-last: 0.9
// message: t = 0.99
// message: der(x) = x ^ 2
// what: x = 1/(1 - t) escapes to infinity at t = 1; rows up to 0.9 are kept
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = x^2;
end M;
