// oleo: linearize $FILE --inputs w --out $OUT/lin.json
// exit: 1
// code: E901
// at: none
// message: `--inputs w`
// what: --inputs naming no input
model M
  parameter Real k = 1;
  input Real u;
  Real x(start = 1, fixed = true);
  output Real y;
equation
  der(x) = -k*x + u;
  y = 2*x;
end M;
