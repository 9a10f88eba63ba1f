// oleo: check $FILE
// exit: 1
// code: E201
// at: 10:12
// message: the range of `i` is a scalar
// what: a `for` range must be a vector (spec 11.2.2): `for i in 1` names no range
model M
  Real x[1];
equation
  for i in 1 loop
    x[i] = i;
  end for;
end M;
