// oleo: check --units=strict $FILE
// exit: 1
// code: E401
// at: 12:3
// message: `phi` is in "rad", `w` in "rad/s"
// what: with --units=strict a unit mismatch is an error (E401, exit 1) at the equation
model AngleEqualsSpeedStrict
  Modelica.Units.SI.Angle phi(start = 0, fixed = true);
  Modelica.Units.SI.AngularVelocity w;
equation
  der(w) = -w;
  phi = w;
end AngleEqualsSpeedStrict;
