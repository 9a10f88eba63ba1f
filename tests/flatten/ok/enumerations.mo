// Enumeration types (spec 4.9.5): literals are the Integers 1..n, a type used as a
// dimension or a range means all its literals, the predefined StateSelect and
// AssertionLevel need no library.
model Enumerations
  type Mode = enumeration(off "switched off", slow, fast) "operating mode";
  type Speed = Mode "a short definition keeps the literals";

  model Part
    parameter Speed m = Mode.slow;
    parameter StateSelect select = StateSelect.prefer;
    parameter Real g[Mode] = {0, 1, 3};
    Real x(start = 1, fixed = true, stateSelect = select);
    Real y[Mode];
  equation
    der(x) = -g[m] * x;
    for e in Mode loop
      y[e] = g[e] * (if e == m then 1 else 0) + Integer(e);
    end for;
    assert(x > 0, "x stays positive", AssertionLevel.warning);
  end Part;

  Part p(m = Mode.fast);
  Mode now = if time < 0.5 then Mode.off else Enumerations.Mode.fast;
  Boolean on = now > Mode.off and now <= Mode.fast;
end Enumerations;
