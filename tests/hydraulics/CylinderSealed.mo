model CylinderSealed
  "Differential cylinder with both ports closed, its housing at s = 0.5 m and its rod driven out at 0.4 mm/s from x = 30 mm (far from mid-stroke): each chamber's pressure follows its own volume, p = p0 + E ln(V(0)/V(t))"
  import Oleo.Hydraulics;
  model Drive "Prescribed rod position s = s0 + v*time (the reaction force is what the cylinder needs)"
    parameter Real s0(unit = "m") = 0.53 "housing at 0.5 m plus x(0) = 30 mm";
    parameter Real v(unit = "m/s") = 4e-4;
    Oleo.Mechanics.Translational.Interfaces.Flange_b flange;
  equation
    flange.s = s0 + v*time;
  end Drive;
  Hydraulics.Actuators.DifferentialCylinder cyl(D_piston = 40e-3, D_rod = 20e-3, stroke = 0.2,
    V_A0 = 2e-5, V_B0 = 2e-5, d = 2000, p_A_start = 100e5, p_B_start = 100e5);
  Hydraulics.Sources.FlowSource closedA(Q = 0) "port A closed";
  Hydraulics.Sources.FlowSource closedB(Q = 0) "port B closed";
  Oleo.Mechanics.Translational.Components.Fixed housing(s0 = 0.5) "not at 0: x is a difference of positions";
  Drive drive;
equation
  connect(closedA.port, cyl.A);
  connect(closedB.port, cyl.B);
  connect(housing.flange, cyl.flange_a);
  connect(drive.flange, cyl.flange_b);
  annotation(experiment(StopTime = 0.5, Interval = 1e-3, Tolerance = 1e-9));
end CylinderSealed;
