// oleo: linearize $FILE --steady --out $OUT/lin.json
// exit: 2
// code: E302
// at: none
// message: no steady state
// what: --steady for a model without an equilibrium
model M
  Real x(start = 0, fixed = true);
equation
  der(x) = 1;
end M;
