// expect: E105 3:22
model M
  parameter Real a = b;
  parameter Real b = a;
  Real x = a;
end M;
