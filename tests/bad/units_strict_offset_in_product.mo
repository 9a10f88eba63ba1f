// oleo: check --units=strict $FILE
// exit: 1
// code: E403
// at: 13:3
// message: `T` is in "degC", an offset unit, and is multiplied
// what: with --units=strict a degC value in a product is an error (E403)
model OffsetInProductStrict
  Modelica.Units.NonSI.Temperature_degC T(start = 20, fixed = true);
  parameter Real G(unit = "W/K") = 2;
  parameter Real C(unit = "J/K") = 100;
  Modelica.Units.SI.Power Q;
equation
  Q = G*T;
  C*der(T) = -Q;
end OffsetInProductStrict;
