// oleo: check $FILE
// exit: 1
// code: E201
// at: 7:18
// what: `fixed` takes a Boolean
model M
  Real x(fixed = 1);
equation
  der(x) = 1;
end M;
