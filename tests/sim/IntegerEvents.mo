model IntegerEvents
  "integer(), floor, ceil, div, mod and rem of time and of a state generate events at their jumps (Modelica 3.6, 3.7.2): a counter fired by integer(time/0.3) > pre(c), and the integer parts of a falling state y = 2.5 - t"
  discrete Integer c(start = 0, fixed = true) "number of multiples of 0.3 passed";
  discrete Real t_event(start = 0, fixed = true) "time of the last firing";
  Integer k "integer(time/0.3)";
  Real x(start = 0, fixed = true) "integral of 1 + k";
  Real m "mod(time, 0.25)";
  Real y(start = 2.5, fixed = true) "falls through 0";
  Real y_ceil "ceil(y)";
  Real y_div "div(y, 1): truncated towards 0";
  Real y_rem "rem(y, 1)";
  Real y_floor "floor(y)";
equation
  der(x) = 1 + k;
  k = integer(time/0.3);
  m = mod(time, 0.25);
  der(y) = -1;
  y_ceil = ceil(y);
  y_div = div(y, 1);
  y_rem = rem(y, 1);
  y_floor = floor(y);
  when integer(time/0.3) > pre(c) then
    c = pre(c) + 1;
    t_event = time;
  end when;
  annotation(experiment(StopTime = 4.9, Interval = 0.01, Tolerance = 1e-8));
end IntegerEvents;
