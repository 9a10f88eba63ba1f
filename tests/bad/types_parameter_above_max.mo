// oleo: simulate $FILE --out $OUT/r.csv --quiet
// exit: 1
// code: E213
// at: 10:48
// message: parameter `ratio` = 1.5 is above its maximum 1
// what: a binding outside the declared max; the error is at the binding
model M
  parameter Real r_max = 1;
  // the bound may use parameters
  parameter Real ratio(min = 0, max = r_max) = 1.5 "fraction, 0..1";
  Real x(start = 1, fixed = true);
equation
  der(x) = -ratio*x;
end M;
