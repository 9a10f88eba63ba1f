// oleo: check $FILE
// exit: 1
// code: E001
// at: 6:9
// what: a string literal without its closing quote
model M "a description that never ends
  Real x;
equation
  x = 1;
end M;
