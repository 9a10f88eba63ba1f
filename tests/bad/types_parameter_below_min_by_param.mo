// oleo: simulate $FILE --out $OUT/r.csv --quiet --param J=-1
// exit: 1
// code: E213
// at: --param J:1:1
// message: parameter `J` = -1 is below its minimum 0
// message: of at least 0
// what: --param gives J a value below the min = 0 it declares: a user error, before any run
model M
  parameter Real J(min = 0) = 1 "inertia";
  Real w(start = 1, fixed = true);
equation
  J*der(w) = -w;
end M;
