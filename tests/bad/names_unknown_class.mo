// oleo: check $FILE
// exit: 1
// code: E101
// at: 7:3
// what: a component of an unknown class
model M
  Resistr r;
end M;
