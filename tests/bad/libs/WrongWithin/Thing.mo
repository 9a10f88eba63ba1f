within Elsewhere;
model Thing
  Real x;
equation
  x = 1;
end Thing;
