// Arrays indexed by Boolean (spec 10.1): `for b in Boolean` runs false then true, and a
// Boolean subscript selects element 1 (false) or 2 (true).
model BooleanIndices
  Real gain[Boolean] = {1, 10};
  Real y[Boolean];
  Boolean late = time > 0.5;
  Real selected = gain[late] * time;
equation
  for b in Boolean loop
    y[b] = if b then 2 * time else -time;
  end for;
  annotation(experiment(StopTime = 1));
end BooleanIndices;
