// oleo: check $FILE
// exit: 1
// code: E201
// at: 7:15
// what: a Boolean bound to a Real
model M
  Boolean b = 2.0;
  Real x;
equation
  x = if b then 1 else 0;
end M;
