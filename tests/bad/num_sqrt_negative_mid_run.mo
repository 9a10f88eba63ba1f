// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 2 --interval 0.1
// exit: 2
// code: E303
// at: 14:3
// csv: $OUT/r.csv
// csv-last: 1
// message: y = sqrt(x)
// what: x = 1.05 - t goes negative at t = 1.05: sqrt leaves its domain; rows up to 1.0 are kept
model M
  Real x(start = 1.05, fixed = true);
  Real y;
equation
  der(x) = -1;
  y = sqrt(x);
end M;
