// oleo: sweep $FILE --vary V=0:20:10 --out $OUT/s.csv
// exit: 0
// code: none
// at: none
// warning: W303
// message: 1 of 3 grid points failed: V = 0 (E302)
// message: `der(v) = -k / V * x - v;` gives inf
// csv: $OUT/s.csv
// csv-last: 20
// what: the same model on a grid whose probe points flatten alike (the fast path, one compiled model): the point V = 0 fails there and again on the slow path, which names its error
model M
  parameter Real V(min = 0) = 1;
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
equation
  der(x) = v;
  der(v) = -k/V*x - v;
end M;
