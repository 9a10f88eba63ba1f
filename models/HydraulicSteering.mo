package HydraulicSteering
  "The nose-gear steering unit of the thesis (section 3.3): a valve-controlled differential cylinder turning the pivot through a 'translation to rotation' lever, and the Somieski gear steered by it, fed by an ideal supply or by the supply unit of HydraulicSupply"

  // The thesis gives the structure ('the steering unit has a similar structure to the
  // retracting unit') but no numbers. The unit here is the valve-cylinder loop of
  // ValveCylinder (4/3 valve, 4 mm orifices, 40/20 mm cylinder, position servo with
  // high-passed load-pressure feedback) acting on the pivot through a lever of r = 0.1 m
  // (Oleo.Mechanics.Translational.Components.IdealLever: x = s0 + r psi, torque r f).
  // The servo holds the commanded steering angle psi_ref (0: straight ahead).

  model SteeringUnit
    "Valve-controlled differential cylinder on a lever: holds the pivot at psi_ref; ports P (supply), T (return), rotational flange to the pivot"
    import Oleo.Hydraulics;
    import Oleo.Mechanics.Translational.Components;
    import SI = Oleo.Units;
    parameter SI.Length r = 0.1 "lever arm of the cylinder about the pivot axis";
    parameter SI.Position s0 = 0.1 "piston position at psi = 0 (mid-stroke)";
    parameter SI.AbsolutePressure p_B0 = 100e5 "initial pressure in chamber B (the valve is centred at rest)";
    parameter Real K_x(unit = "1/m") = 20 "servo position gain (5 cm error: full spool)";
    parameter Real K_p(unit = "1/Pa") = 2e-8 "servo gain of the high-passed load pressure (damping)";
    Hydraulics.Interfaces.Port P "supply pressure port";
    Hydraulics.Interfaces.Port T "return port";
    Oleo.Mechanics.Rotational.Interfaces.Flange_b flange "to the pivot (the torsion link)";
    Oleo.Blocks.Interfaces.RealInput psi_ref(unit = "rad") "commanded steering angle";
    Hydraulics.Valves.DirectionalValve43 valve(Q_nom = 20e-3/60, dp_nom = 35e5, u_lap = 0, G_leak = 1e-14)
      "4/3 proportional valve, closed centre";
    Hydraulics.Valves.Orifice orificeA(diameter = 4e-3) "inlet/outlet orifice of chamber A";
    Hydraulics.Valves.Orifice orificeB(diameter = 4e-3) "inlet/outlet orifice of chamber B";
    Hydraulics.Actuators.DifferentialCylinder cylinder(D_piston = 40e-3, D_rod = 20e-3, stroke = 0.2,
      V_A0 = 2e-5, V_B0 = 2e-5, d = 1000, G_int = 0,
      p_B_start = p_B0,
      p_A_start = (p_B0*cylinder.A_B + cylinder.p_amb*(cylinder.A_A - cylinder.A_B))/cylinder.A_A)
      "steering cylinder, starting at rest in force balance";
    Hydraulics.Sensors.PressureSensor pressureA;
    Hydraulics.Sensors.PressureSensor pressureB;
    Components.Fixed housing(s0 = 0) "cylinder mounting on the strut";
    Oleo.Mechanics.Translational.Components.IdealLever lever(r = r, s0 = s0) "translation to rotation";
    ValveCylinder.ServoController controller(r = cylinder.A_B/cylinder.A_A, K_x = K_x, K_p = K_p)
      "position servo with load-pressure feedback";
  equation
    connect(P, valve.P);
    connect(valve.T, T);
    connect(valve.A, orificeA.port_a);
    connect(orificeA.port_b, cylinder.A);
    connect(valve.B, orificeB.port_a);
    connect(orificeB.port_b, cylinder.B);
    connect(cylinder.A, pressureA.port);
    connect(cylinder.B, pressureB.port);
    connect(housing.flange, cylinder.flange_a);
    connect(cylinder.flange_b, lever.flangeT);
    connect(lever.flangeR, flange);
    controller.x_ref = s0 + r*psi_ref;
    controller.x = cylinder.x;
    connect(pressureA.p, controller.p_A);
    connect(pressureB.p, controller.p_B);
    connect(controller.u, valve.u);
    annotation(Documentation(info = "<html>
<pre>
  x = s0 + r psi                      (lever; x: piston position, 0.2 m stroke)
  tau_pivot = r f                     (f: cylinder force on the rod, extending)
  f = p_A A_A - p_B A_B - p_amb (A_A - A_B) - d v
  V_A/E der(p_A) = q_A - A_A v,   V_B/E der(p_B) = q_B + A_B v
  u_spool = limit(K_x (x_cmd - x) - K_p (p_L - p_L,lowpass)),   x_ref = s0 + r psi_ref
</pre>
<p>With the valve centred the oil columns are springs: k_h = E (A_A^2/V_A + A_B^2/V_B) on the
rod, r^2 k_h about the pivot (about 2.8e5 N.m/rad at mid-stroke with E = 1.5e9 Pa), which adds
to the torsion link; the servo and the orifices add damping.</p>
</html>"));
  end SteeringUnit;

  model GearWithSteering
    "ShimmyPulse (Somieski gear, lateral-shift pulse) held straight by the steering unit, supplied at constant pressure"
    import SI = Oleo.Units;
    extends ShimmyPulse(c = -1e5);
    parameter SI.AbsolutePressure p_supply = 206e5 "supply pressure (absolute; 3000 psi system)";
    SteeringUnit steering "steering cylinder on the pivot";
    Oleo.Hydraulics.Sources.PressureSource supply(p = p_supply) "ideal supply";
    Oleo.Hydraulics.Sources.Tank tank;
    Oleo.Blocks.Sources.Constant straight(k = 0) "steering command: straight ahead";
  equation
    connect(supply.port, steering.P);
    connect(steering.T, tank.port);
    connect(steering.flange, inertia.flange_a);
    connect(straight.y, steering.psi_ref);
    annotation(experiment(StopTime = 0.5, Interval = 2.5e-4, Tolerance = 1e-6));
  end GearWithSteering;

  model GearWithSupply
    "ShimmyPulse with the steering unit fed by the supply unit (pump, relief valves, check valve, accumulator) of HydraulicSupply, charged from rest before the pulse"
    import SI = Oleo.Units;
    extends ShimmyPulse(c = -1e5, pulse_start = 1.5);
    SteeringUnit steering "steering cylinder on the pivot";
    HydraulicSupply.SupplyUnit supply "pump, relief valves, check valve, accumulator, tank";
    Oleo.Blocks.Sources.Constant straight(k = 0) "steering command: straight ahead";
  equation
    connect(supply.P, steering.P);
    connect(steering.T, supply.T);
    connect(steering.flange, inertia.flange_a);
    connect(straight.y, steering.psi_ref);
    // Tolerance 1e-8: at 1e-6 IDA's Newton iteration stalls at t = 1.522 s (after the pulse,
    // while the valve edges cross their laminar region), with the dense and the sparse
    // solver alike; the ideal-supply variant runs at 1e-6. Not yet understood.
    annotation(experiment(StopTime = 2, Interval = 5e-4, Tolerance = 1e-8));
  end GearWithSupply;
end HydraulicSteering;
