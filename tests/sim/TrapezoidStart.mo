model TrapezoidStart "The period logic of Modelica.Blocks.Sources.Trapezoid (the signal of MSL's TrapezoidVoltage): count and T_start set by an initial algorithm and by a when. Started 0.7 s after startTime, the run begins 0.2 s into a period: without the initial algorithm T_start would stay 0 until the first event"
  parameter Real V = 10 "amplitude";
  parameter Real offset = 1;
  parameter Real rising = 0.1;
  parameter Real width = 0.2;
  parameter Real falling = 0.1;
  parameter Real period = 0.5;
  parameter Real startTime = -0.7;
  discrete Real T_start "start time of the current period";
  Integer count "period count";
  Real v;
initial algorithm
  count := integer((time - startTime) / period);
  T_start := startTime + count * period;
equation
  when time >= T_start + period then
    count = pre(count) + 1;
    T_start = time;
  end when;
  v = offset + (if time < startTime then 0 else if time < T_start + rising then V * (time - T_start) / rising else if time < T_start + rising + width then V else if time < T_start + rising + width + falling then V * (T_start + rising + width + falling - time) / falling else 0);
end TrapezoidStart;
