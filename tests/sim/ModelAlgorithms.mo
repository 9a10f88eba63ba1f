// Algorithm sections in a model: straight-line assignments that read earlier ones, an
// `if` statement that leaves a variable at its value before the section, a `for` loop, a
// `when` statement counting ticks, and asserts that only hold inside their `if` branches
// (of a statement and of an equation).
model ModelAlgorithms
  Real x(start = 1, fixed = true);
  Real a;
  Real b;
  Real c;
  Real total;
  Integer ticks(start = 0, fixed = true);
  Real held(start = 0, fixed = true);
equation
  der(x) = -x;
  // Asserts in an `if` equation hold only in their branch (x(0.5) = 0.607).
  if time > 0.5 then
    assert(x < 0.65, "after t = 0.5, x has decayed below 0.65");
  else
    assert(x > 0.6, "until t = 0.5, x stays above 0.6");
  end if;
algorithm
  a := 2 * x;
  b := a + 0.5;
  if time > 0.5 then
    c := -b;
  else
    c := b;
    assert(c >= 0, "c is the positive branch");
  end if;
  total := 0;
  for i in 1:4 loop
    total := total + i * a;
  end for;
algorithm
  when sample(0.25, 0.25) then
    ticks := pre(ticks) + 1;
    held := ticks * 10;
  end when;
  annotation(experiment(StopTime = 1, Interval = 0.01, Tolerance = 1e-9));
end ModelAlgorithms;
