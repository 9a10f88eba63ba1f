// oleo: check $FILE
// exit: 0
// code: none
// at: none
// warning: W401 15:3
// message: `phi` is in "rad", `w` in "rad/s"
// what: an angle equated with an angular speed (issue 13): the sides differ by 1/s; a warning by default, the check still succeeds
model AngleEqualsSpeed
  Modelica.Units.SI.Angle phi(start = 0, fixed = true);
  Modelica.Units.SI.AngularVelocity w;
  parameter Modelica.Units.SI.Time T = 0.5;
equation
  T*der(w) + w = 0;
  // meant: der(phi) = w
  phi = w;
end AngleEqualsSpeed;
