// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E304
// at: 12:3
// message: taxiing speed must be positive
// what: an assertion on a parameter that fails at once
model M
  parameter Real V = -1 "taxiing speed";
  Real x(start = 0, fixed = true);
equation
  der(x) = V;
  assert(V > 0, "taxiing speed must be positive");
end M;
