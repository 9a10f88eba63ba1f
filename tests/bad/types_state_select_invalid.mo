// oleo: check $FILE
// exit: 1
// code: E201
// at: 7:24
// what: a stateSelect that is not a StateSelect value
model M
  Real x(stateSelect = 7);
equation
  der(x) = 1;
end M;
