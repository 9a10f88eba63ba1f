// oleo: check $FILE
// exit: 1
// code: E207
// at: 8:22
// message: parameter `p` is bound to `time + 1`, which depends on `time`
// what: a parameter whose binding varies with time (it used to keep its first value silently)
model M
  parameter Real p = time + 1;
  Real x(start = 0, fixed = true);
equation
  der(x) = p;
end M;
