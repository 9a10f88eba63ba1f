// oleo: linearize $FILE --format xlsx --out $OUT/lin.json
// exit: 1
// code: E901
// at: none
// what: --format that does not exist
model M
  parameter Real k = 1;
  input Real u;
  Real x(start = 1, fixed = true);
  output Real y;
equation
  der(x) = -k*x + u;
  y = 2*x;
end M;
