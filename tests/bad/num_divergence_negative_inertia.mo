// oleo: simulate $FILE --out $OUT/r.csv --quiet --stop 5 --interval 0.5 --param J=-1
// exit: 2
// code: E305
// at: 14:8
// csv: $OUT/r.csv
// csv-last: 3
// message: the solution diverges at t = 3.
// message: beyond --max-abs 1e15 nominal units
// what: a negative inertia (J has no min here) turns the oscillator x'' = -c/J x into growth e^(10 t), past 1e15 at t = 3.45: the run stops there, not with 1e292 and exit 0
model M
  parameter Real J = 1;
  parameter Real c = 100;
  Real x(start = 1, fixed = true);
  Real v(start = 0, fixed = true);
  Real a;
equation
  der(x) = v;
  der(v) = a;
  J*a = -c*x;
end M;
