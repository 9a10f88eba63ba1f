// oleo: check $FILE
// exit: 0
// code: none
// at: none
// warning: W201 13:50
// warning: W201 14:48
// message: connector `cylinder.flange_a` is connected to nothing: its flow `f` is zero there
// message: connector `load.flange_b` is connected to nothing
// what: a cylinder pushing a mass with its housing left open: balanced, but each open connector is a warning
model M
  Oleo.Hydraulics.Sources.PressureSource supply(p = 50e5);
  Oleo.Hydraulics.Sources.Tank tank;
  Oleo.Hydraulics.Actuators.DifferentialCylinder cylinder(D_piston = 40e-3, D_rod = 20e-3, stroke = 0.2);
  Oleo.Mechanics.Translational.Components.Mass load(m = 10, s(start = 0.1, fixed = true), v(start = 0, fixed = true));
equation
  connect(supply.port, cylinder.A);
  connect(tank.port, cylinder.B);
  connect(cylinder.flange_b, load.flange_a);
end M;
