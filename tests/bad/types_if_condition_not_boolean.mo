// oleo: check $FILE
// exit: 1
// code: E201
// at: 9:10
// what: an `if` condition that is a number
model M
  Real x;
equation
  x = if 3 then 1 else 2;
end M;
