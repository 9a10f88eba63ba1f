// oleo: check $FILE
// exit: 0
// code: none
// at: none
// warning: W402 10:17
// message: unknown unit `meter`
// message: did you mean `m`?
// what: a spelled-out unit name (`meter`): W402 naming the symbol to write
model UnknownUnitSymbol
  Real x(unit = "meter", start = 1, fixed = true);
equation
  der(x) = -x;
end UnknownUnitSymbol;
