// oleo: check $FILE
// exit: 1
// code: E005
// at: 9:3
// message: not supported yet
// what: `stream` connector variables
connector FluidPort
  Real p;
  stream Real h;
  flow Real m;
end FluidPort;
model M
  FluidPort a;
equation
  a.p = 1;
  a.h = 2;
end M;
