model CheckValveLaminar
  "Check valve cracking at 0 and fully open at 1 Pa, swept from -80 to +80 Pa: the seat flow through the laminar region (|dp| < dp_tr = 28 Pa for A_max = 10 mm2, ISO VG 46) into the turbulent law"
  import Oleo.Hydraulics;
  parameter Real p_b = 50e5 "downstream pressure [Pa]";
  parameter Real dp_max = 80 "largest pressure difference of the sweep [Pa]";
  Hydraulics.Sources.SignalPressureSource upstream;
  Hydraulics.Valves.CheckValve check(p_crack = 0, dp_open = 1, A_max = 1e-5, G_leak = 1e-14,
    q(nominal = 1e-6), orifice(q(nominal = 1e-6)));
  Hydraulics.Sources.PressureSource downstream(p = p_b);
equation
  upstream.p_in = p_b + dp_max*(2*time - 1);
  connect(upstream.port, check.port_a);
  connect(check.port_b, downstream.port);
  annotation(experiment(StopTime = 1, Interval = 1e-3, Tolerance = 1e-8));
end CheckValveLaminar;
