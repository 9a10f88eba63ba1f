// oleo: simulate --units=strict $FILE -o $OUT/r.csv
// exit: 1
// code: E401
// at: 12:3
// message: `p` is in "Pa", `F_spring` in "N"
// what: simulate with --units=strict stops before simulating at a Pa + N sum
model PressurePlusForceStrict
  parameter Modelica.Units.SI.Pressure p = 2e5;
  parameter Modelica.Units.SI.Force F_spring = 50;
  Modelica.Units.SI.Force F;
equation
  F = p + F_spring;
end PressurePlusForceStrict;
