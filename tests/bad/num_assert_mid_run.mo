// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 2 --interval 0.1
// exit: 2
// code: E304
// at: 14:3
// csv: $OUT/r.csv
// csv-last: 0.4
// message: x must stay below 0.5
// message: t = 0.5
// what: an assertion that becomes false at t = 0.5; rows before it are kept
model M
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
  assert(x < 0.5, "x must stay below 0.5");
end M;
