model DisplayUnits
  "Closed-form signals in SI units whose display units differ (for tests/display_units.rs): phi = w t [rad, shown in deg], p = p0 + dp t [Pa, bar], T = T0 + dT t [K, degC], Q = Q0 (1 + t/tau) [m3/s, l/min]"
  parameter Modelica.Units.SI.AngularVelocity w = Modelica.Constants.pi;
  parameter Modelica.Units.SI.Pressure p0 = 2.5e5;
  parameter Real dp(unit = "Pa/s") = 1e5;
  parameter Modelica.Units.SI.Temperature T0 = 300;
  parameter Real dT(unit = "K/s") = 1;
  parameter Modelica.Units.SI.VolumeFlowRate Q0 = 1e-3;
  parameter Modelica.Units.SI.Time tau = 1;
  parameter Modelica.Units.SI.Velocity v = 1;
  Modelica.Units.SI.Angle phi "displayUnit deg from its type";
  Modelica.Units.SI.Pressure p "displayUnit bar from its type";
  Modelica.Units.SI.Temperature T(displayUnit = "degC");
  Modelica.Units.SI.VolumeFlowRate Q(displayUnit = "l/min");
  Modelica.Units.SI.Length x(start = 0, fixed = true) "no displayUnit";
  Real n "no unit";
equation
  phi = w*time;
  p = p0 + dp*time;
  T = T0 + dT*time;
  Q = Q0*(1 + time/tau);
  der(x) = v;
  n = 2*time/tau;
end DisplayUnits;
