// oleo: check $FILE
// exit: 1
// code: E202
// at: 7:10
// what: a misspelled attribute
model M
  Real x(strat = 0);
equation
  der(x) = 1;
end M;
