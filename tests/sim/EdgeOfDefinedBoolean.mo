// `when edge(off)` where `off` is defined by an equation that changes at the same event
// (the MSL's switch with arc): the edge is seen in the event iteration, and a discrete
// time initialised to -1e60 (not a divergence) records it.
model EdgeOfDefinedBoolean
  Boolean off = time > 0.3;
  discrete Real tOff(start = -1e60, fixed = true);
  Real sinceOff = if off then time - tOff else 0;
equation
  when edge(off) then
    tOff = time;
  end when;
  annotation(experiment(StopTime = 1, Interval = 0.01));
end EdgeOfDefinedBoolean;
