// oleo: sweep $FILE --vary V=-2:-1:1 --out $OUT/s.csv
// exit: 1
// code: E213
// at: --param V:1:1
// message: parameter `V` = -2 is below its minimum 0
// message: at the grid point V = -2
// what: every grid point fails (all below V's min): the sweep fails with the first point's error
model M
  parameter Real V(min = 0) = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -V*x;
end M;
