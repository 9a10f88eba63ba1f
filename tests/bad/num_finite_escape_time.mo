// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 2 --interval 0.1
// exit: 2
// code: E305
// at: 11:8
// csv: $OUT/r.csv
// csv-last: 0.9
// message: t = 0.99
// message: `x` =
// what: x = 1/(1 - t) escapes to infinity at t = 1: it passes --max-abs (1e15) just before; rows up to 0.9 are kept
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = x^2;
end M;
