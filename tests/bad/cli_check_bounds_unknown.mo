// oleo: simulate $FILE --out $OUT/r.csv --quiet --check-bounds=maybe
// exit: 1
// code: none
// at: none
// message: maybe
model M
  Real x(start = 1, fixed = true);
equation
  der(x) = -x;
end M;
