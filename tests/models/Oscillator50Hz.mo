// A lightly damped 50 Hz oscillator with no experiment annotation: the default output
// interval must resolve it. Eigenvalues -0.05 ± j sqrt(w^2 - 0.05^2), i.e. 50.0000 Hz.
model Oscillator50Hz
  parameter Real w = 2*Modelica.Constants.pi*50 "natural frequency [rad/s]";
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Real e "energy-like, not a state";
equation
  der(x) = v;
  der(v) = -w^2*x - 0.1*v;
  e = v^2 + w^2*x^2;
end Oscillator50Hz;
