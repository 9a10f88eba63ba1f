// oleo: check $FILE
// exit: 1
// code: E001
// at: 9:10
// what: `:=` belongs in algorithms, not equations
model M
  Real x(start = 0);
equation
  der(x) := 1;
end M;
