// oleo: sweep $FILE --vary k=1:abc:1 --out $OUT/s.csv
// exit: 1
// code: E901
// at: none
// what: --vary that is not START:STOP:STEP
model M
  parameter Real k = 1;
  Real x(start = 1, fixed = true);
equation
  der(x) = -k*x;
end M;
