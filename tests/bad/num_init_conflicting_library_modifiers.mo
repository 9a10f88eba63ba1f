// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 1
// exit: 2
// code: E302
// at: 10:36
// message: `a.phi = 0.0 (fixed start)` is redundant
// message: determined by: b.phi = 0.5 (fixed start)
// what: two rigidly coupled library inertias, each with a fixed start angle set in the user's modifier: the conflict points at the user's modifier, not into the library
model M
  import Oleo.Mechanics.Rotational.Components.Inertia;
  Inertia a(phi(start = 0, fixed = true));
  Inertia b(phi(start = 0.5, fixed = true));
equation
  connect(a.flange_b, b.flange_a);
end M;
