// oleo: check $FILE
// exit: 1
// code: E004
// at: 6:14
// what: an unknown escape in a string
model M "bad \q escape"
  Real x;
equation
  x = 1;
end M;
