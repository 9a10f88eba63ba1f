// oleo: check $FILE
// exit: 0
// code: none
// at: none
// warning: W402 12:19
// message: unit = "N*m" of `tau` is not a Modelica unit expression
// message: write products with a dot: `N.m`
// what: a unit string that is not a Modelica unit expression (`*` for `.`): W402 at the string, the unit is then inferred
model BadUnitString
  Modelica.Units.SI.Angle phi(start = 0.1, fixed = true);
  Modelica.Units.SI.AngularVelocity w(start = 0, fixed = true);
  Real tau(unit = "N*m");
  parameter Modelica.Units.SI.Inertia J = 2;
  parameter Modelica.Units.SI.RotationalSpringConstant c = 100;
equation
  der(phi) = w;
  J*der(w) = tau;
  tau = -c*phi;
end BadUnitString;
