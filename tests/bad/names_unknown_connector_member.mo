// oleo: check $FILE
// exit: 1
// code: E102
// at: 19:13
// what: connect() of a connector that does not exist
connector Pin
  Real v;
  flow Real i;
end Pin;
model Two
  Pin p, n;
equation
  p.i + n.i = 0;
  p.v - n.v = p.i;
end Two;
model M
  Two a, b;
equation
  connect(a.pp, b.n);
end M;
