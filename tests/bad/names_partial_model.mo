// oleo: check $FILE
// exit: 1
// code: E106
// at: none
// what: the only model is partial
partial model M
  Real x;
equation
  x = 1;
end M;
