// oleo: linearize $FILE --at t=2 --out $OUT/l.json
// exit: 0
// code: none
// at: none
// warning: W301 9:8
// message: `p` =
// what: linearize --at simulates to its operating point with the run's checks (their defaults): the pressure leaving its min = 0 on the way is a warning
model M
  Real p(min = 0, start = 1, fixed = true) "absolute pressure";
  Real w(start = 0, fixed = true);
equation
  der(p) = -1 - w;
  der(w) = -w;
end M;
