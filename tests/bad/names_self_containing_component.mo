// oleo: check $FILE
// exit: 1
// code: E105
// at: 8:3
// what: a model containing a component of its own type
model M
  Real x;
  M inner_copy;
equation
  x = 1;
end M;
