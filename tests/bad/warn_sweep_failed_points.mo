// oleo: sweep $FILE --vary V=-10:20:10 --out $OUT/s.csv
// exit: 0
// code: none
// at: none
// warning: W303
// message: 2 of 4 grid points failed: V = -10 (E213); V = 0 (E302)
// message: parameter `V` = -10 is below its minimum 0
// message: 4 grid points, 0 unstable, 2 failed
// csv: $OUT/s.csv
// csv-last: 20
// what: a sweep through a point below V's min (E213) and one where the equations divide by zero (E302): the map is written, the failed rows hold NaN and their code, one warning names them
model M
  parameter Real V(min = 0) = 1;
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
equation
  der(x) = v;
  der(v) = -k/V*x - v;
end M;
