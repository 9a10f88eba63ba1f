// oleo: check $FILE
// exit: 1
// code: E104
// at: 13:11
// what: an inherited element declared again with another type
model Base
  Real x;
equation
  x = 1;
end Base;
model M
  extends Base;
  Integer x;
end M;
