// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 2 --interval 0.1 --max-abs 1e300
// exit: 2
// code: E305
// at: 11:8
// csv: $OUT/r.csv
// csv-last: 0.9
// message: escapes to infinity near t = 0.99
// message: `x` =
// what: with --max-abs out of reach, x = 1/(1 - t) makes the solver fail just before t = 1: the failure is recognised as a finite escape time (x far above its start, growing by e in a tiny fraction of the run)
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = x^2;
end M;
