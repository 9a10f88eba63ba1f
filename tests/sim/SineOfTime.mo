model SineOfTime "No states: an algebraic function of time, and a discrete variable that counts its crossings of 0.5"
  Real y;
  discrete Integer crossings(start = 0, fixed = true);
equation
  y = sin(time);
  when y > 0.5 then
    crossings = pre(crossings) + 1;
  end when;
end SineOfTime;
