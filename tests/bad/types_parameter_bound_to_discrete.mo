// oleo: check $FILE
// exit: 1
// code: E207
// at: 9:22
// message: depends on `d`, a discrete variable that changes at events
// what: a parameter bound to a discrete variable
model M
  discrete Real d(start = 1, fixed = true);
  parameter Real p = d;
  Real x(start = 0, fixed = true);
equation
  when time > 0.5 then
    d = 2;
  end when;
  der(x) = p;
end M;
