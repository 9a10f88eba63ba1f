// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 1
// code: E208
// at: 12:21
// what: reinit() of a variable that is not a state
model M
  Real x;
  Real y(start = 0, fixed = true);
equation
  x = time;
  der(y) = 1;
  when y > 0.5 then reinit(x, 0); end when;
end M;
