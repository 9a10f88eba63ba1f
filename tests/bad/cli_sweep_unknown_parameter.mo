// oleo: sweep $FILE --vary nosuch=1:2:1 --out $OUT/s.csv
// exit: 1
// code: E202
// at: none
// message: nosuch
// what: --vary of a parameter that does not exist
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
