package HydraulicSupply
  "Hydraulic supply unit of the thesis (section 3.3, fig. 3.3): constant-speed pump from the tank, protecting relief valve at the pump outlet, check valve, accumulator and system relief valve; and a test bench with a consumer drawing a flow pulse"

  // Interpretation of fig. 3.3 (the thesis gives no numbers; values here are typical of a
  // 3000 psi (206.8 bar) aircraft system, all pressures absolute):
  //   tank -> pump (ideal, constant speed, 12 cm3/rev at 3750 rpm = 45 l/min)
  //        -> pump line volume, protecting relief valve (cracks at 240 bar) back to the tank
  //        -> check valve (no back flow from the accumulator into the pump line)
  //        -> system line volume, accumulator (100 bar precharge, 1 l), system relief
  //           valve (cracks at 200 bar, full 60 l/min at 210 bar: it regulates the
  //           system pressure, since a constant-displacement pump has no compensator)
  //        -> port P to the consumers; port T returns to the tank.
  // The check valve is where the thesis puts the priority between retraction and
  // steering; with one consumer it simply keeps the accumulator charged when the pump
  // line pressure drops.

  model SupplyUnit "Pump, relief valves, check valve, accumulator and tank, with ports P (pressure) and T (return)"
    import Oleo.Hydraulics;
    parameter Real displacement(unit = "m3") = 12e-6 "pump displacement per revolution";
    parameter Modelica.Units.SI.AngularVelocity speed(displayUnit = "rev/min") = 3750*Modelica.Constants.pi/30
      "pump (engine gearbox) speed: 3750 rpm";
    parameter Real p_system(unit = "Pa") = 200e5 "cracking pressure of the system relief valve";
    parameter Real p_protect(unit = "Pa") = 240e5 "cracking pressure of the protecting relief valve";
    Hydraulics.Interfaces.Port P "pressure line to the consumers";
    Hydraulics.Interfaces.Port T "return line from the consumers";
    Hydraulics.Sources.Tank tank "reservoir (ambient pressure)";
    Hydraulics.Pumps.ConstantSpeedPump pump(D = displacement/(2*Modelica.Constants.pi),
      w_nom = speed, G_leak = 1.8e-12) "engine-driven pump (95 % volumetric efficiency at 206 bar)";
    Hydraulics.Vessels.Volume pumpLine(V = 0.2e-3) "pump outlet line";
    Hydraulics.Valves.ReliefValve reliefProtect(p_crack = p_protect, dp_open = 10e5, Q_nom = 60e-3/60)
      "protecting relief valve at the pump outlet";
    Hydraulics.Valves.CheckValve check(p_crack = 0.5e5, dp_open = 2e5, A_max = 1e-4) "check valve pump line -> system";
    Hydraulics.Vessels.Volume systemLine(V = 0.5e-3) "system pressure line";
    Hydraulics.Vessels.Accumulator accumulator(p0 = 100e5, V0 = 1e-3, n = 1.4, V_dead = 2e-5) "gas-charged accumulator";
    Hydraulics.Valves.ReliefValve reliefSystem(p_crack = p_system, dp_open = 10e5, Q_nom = 60e-3/60)
      "system relief valve: holds the system pressure";
    Hydraulics.Sensors.PressureSensor pressure "system pressure";
  equation
    connect(tank.port, pump.port_a);
    connect(pump.port_b, pumpLine.port_a);
    connect(pumpLine.port_b, reliefProtect.port_a);
    connect(reliefProtect.port_b, tank.port);
    connect(pumpLine.port_a, check.port_a);
    connect(check.port_b, systemLine.port_a);
    connect(systemLine.port_a, accumulator.port);
    connect(systemLine.port_b, reliefSystem.port_a);
    connect(reliefSystem.port_b, tank.port);
    connect(systemLine.port_b, pressure.port);
    connect(systemLine.port_b, P);
    connect(T, tank.port);
  end SupplyUnit;

  model SupplyTest
    "The supply unit starting from rest (all at ambient pressure) with a consumer, a variable orifice P -> T that draws about 70 l/min at 200 bar from t = 2 s to 2.5 s (more than the pump's 45 l/min: the accumulator covers the difference)"
    import Oleo.Hydraulics;
    SupplyUnit supply;
    Hydraulics.Valves.VariableOrifice consumer(A_max = 9e-6) "consumer (e.g. a cylinder moving) as an orifice";
    Oleo.Blocks.Sources.Pulse demand(amplitude = 1, width = 50, period = 1, nperiod = 1, startTime = 2)
      "consumer opening: 1 from 2 s to 2.5 s";
    Hydraulics.Sensors.FlowSensor consumerFlow;
  equation
    connect(supply.P, consumerFlow.port_a);
    connect(consumerFlow.port_b, consumer.port_a);
    connect(consumer.port_b, supply.T);
    connect(demand.y, consumer.opening);
    annotation(experiment(StopTime = 4, Interval = 1e-3, Tolerance = 1e-6));
  end SupplyTest;
end HydraulicSupply;
