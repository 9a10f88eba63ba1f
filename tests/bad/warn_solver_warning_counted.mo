// oleo: simulate $FILE --out $OUT/r.csv --stop 1 --interval 0.05
// exit: 0
// code: none
// at: none
// warning: W302
// message: some root functions identically 0
// message: (issued 10 times)
// what: a relation on a variable that stays exactly 0 (x > 0) is a root function identically zero after each of the 10 sample events: SUNDIALS says so after every re-initialisation, oleo once with the count
model M
  Real x(start = 0, fixed = true);
  Real y;
  discrete Integer n(start = 0, fixed = true);
equation
  der(x) = 0;
  y = if x > 0 then 1 else 2;
  when sample(0, 0.1) then
    n = pre(n) + 1;
  end when;
end M;
