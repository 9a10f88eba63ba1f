// oleo: check $FILE
// exit: 0
// code: none
// at: none
// warning: W403 18:3
// message: `T` is in "degC", an offset unit, and is multiplied
// no-warning: W401
// what: a temperature in degC multiplied by a coefficient (issue 13): the heat flow depends on where 0 degC is; sums and equations of degC values stay allowed
model OffsetInProduct
  Modelica.Units.NonSI.Temperature_degC T(start = 20, fixed = true);
  Modelica.Units.NonSI.Temperature_degC T_mean;
  parameter Modelica.Units.NonSI.Temperature_degC T_ambient = 15;
  parameter Real G(unit = "W/K") = 2 "thermal conductance";
  parameter Real C(unit = "J/K") = 100 "heat capacity";
  Modelica.Units.SI.Power Q "heat flow to the ambient";
equation
  T_mean = 0.5*(T + T_ambient);
  Q = G*T;
  C*der(T) = -Q;
end OffsetInProduct;
