// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 0
// code: none
// at: none
// warning: W202 10:18
// message: `x` = 1.0 (start)
// message: `v` = 0.0 (default start)
// what: two states, no initial condition: their start values are used, and named (as Dymola and OpenModelica report it)
model M
  Real x(start = 1);
  Real v;
equation
  der(x) = v;
  der(v) = -x;
end M;
