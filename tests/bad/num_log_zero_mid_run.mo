// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 3 --interval 0.25
// exit: 2
// code: E303
// at: none
// csv: $OUT/r.csv
// csv-last: 1.75
// message: y = log(x)
// what: log(x) with x = 2 - t reaching 0 at t = 2; rows up to 2.0 are kept
model M
  Real x(start = 2, fixed = true);
  Real y;
equation
  der(x) = -1;
  y = log(x);
end M;
