// oleo: check $FILE
// exit: 1
// code: E101
// at: 7:11
// what: extends from a library that is not on the path
model M
  extends Modelica.Electrical.Analog.Interfaces.OnePort;
end M;
