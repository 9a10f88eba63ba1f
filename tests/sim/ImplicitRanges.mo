// `for` loops and reductions whose iterator has no range: it ranges over the size of the
// array dimension it indexes (spec 10.4.1.2, 11.2.2.2).
model ImplicitRanges
  parameter Real k[4] = {1, 2, 3, 4};
  parameter Real m[2, 3] = [1, 2, 3; 4, 5, 6];
  Real x[4](each start = 1, each fixed = true);
  Real total = sum(k[i] for i) "10";
  Real rowSums[2] = {sum(m[r, c] for c) for r} "6, 15";
  Real weighted;
  record Pair
    Real v[3];
  end Pair;
  parameter Pair p(v = {1, 1, 2});
  Real pairSum = sum(p.v[n] for n) "4: the iterator indexes the second part";
equation
  for i loop
    der(x[i]) = -k[i] * x[i];
  end for;
algorithm
  weighted := 0;
  for j loop
    weighted := weighted + j * k[j];
  end for;
  annotation(experiment(StopTime = 0.5, Tolerance = 1e-9));
end ImplicitRanges;
