// oleo: simulate $FILE --out $OUT/r.csv --stop 2 --interval 0.1
// exit: 0
// code: none
// at: none
// warning: W301 13:8
// no-warning: W302
// message: `p` =
// message: below its minimum 0
// message: reported once per variable
// message: 1 variable out of bounds
// what: an absolute pressure declared min = 0 falls through 0 at t = 1: one warning (not one per step), the run goes on and its summary counts it
model M
  Real p(min = 0, start = 1, fixed = true, unit = "Pa") "absolute pressure";
  Real q(max = 10, start = 0, fixed = true) "stays inside";
equation
  der(p) = -1;
  der(q) = 1;
end M;
