within Oleo.Blocks.Sources;
block Pulse "Periodic pulse: y = offset + amplitude during the first width % of every period from startTime, else offset"
  parameter Real amplitude = 1 "amplitude of the pulse";
  parameter Real width(min = 1e-60, max = 100) = 50 "width of the pulse in % of the period";
  parameter Oleo.Units.Time period(min = 1e-60, start = 1) = 1 "time for one period [s]";
  parameter Integer nperiod = -1 "number of periods (< 0: infinitely many)";
  extends Oleo.Blocks.Interfaces.SignalSource;
  Oleo.Units.Time T_width = period*width/100 "duration of the pulse [s]";
  discrete Oleo.Units.Time T_start(start = startTime, fixed = true) "start time of the current period [s]";
  Integer count(start = 0, fixed = true) "number of periods started so far";
equation
  when sample(startTime, period) then
    T_start = time;
    count = pre(count) + 1;
  end when;
  y = offset + (if time < startTime or nperiod == 0 or (nperiod > 0 and count > nperiod) then 0
                else if time < T_start + T_width then amplitude
                else 0);
  annotation(Documentation(info = "<html>
<p>Pulse train with the output of <code>Modelica.Blocks.Sources.Pulse</code>:</p>
<pre>
  y = offset + amplitude   for T_start &lt;= time &lt; T_start + period*width/100
  y = offset               otherwise, and before startTime, and after nperiod periods
  T_start = startTime + k*period, k = 0, 1, ... (the start of the current period)
</pre>
<p>The MSL counts periods with <code>integer((time - startTime)/period)</code> in a
<code>when</code> condition and an <code>initial algorithm</code>; here the period starts
are the events of <code>sample(startTime, period)</code>, which needs no initial algorithm, and <code>count</code> is the number of periods started (the pulse is on while
<code>count &lt;= nperiod</code>). The pulse end is a state event of the relation
<code>time &lt; T_start + T_width</code>.</p>
</html>"));
end Pulse;
