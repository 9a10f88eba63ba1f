// oleo: check $FILE
// exit: 0
// code: none
// at: none
// warning: W401 17:3
// message: `p` is in "Pa", `F_spring` in "N"
// message: terms of a sum have different units
// what: Pa added to N (issue 13): a piston force that forgot the area
model PressurePlusForce
  parameter Modelica.Units.SI.Pressure p = 2e5;
  parameter Modelica.Units.SI.Area A = 1e-3;
  parameter Modelica.Units.SI.Force F_spring = 50;
  Modelica.Units.SI.Force F "net force on the piston";
  Modelica.Units.SI.Force F_ok;
equation
  F_ok = p*A - F_spring;
  F = p - F_spring;
end PressurePlusForce;
