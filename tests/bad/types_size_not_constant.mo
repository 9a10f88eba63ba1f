// oleo: check $FILE
// exit: 1
// code: E207
// at: 8:10
// what: an array size that is a variable
model M
  Real n = time;
  Real x[n];
equation
  x = {1};
end M;
