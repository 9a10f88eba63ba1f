// oleo: simulate $FILE --out $OUT/r.csv --quiet --max-abs 0
// exit: 1
// code: E901
// at: none
// message: `--max-abs 0` must be a positive number
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
end M;
