// oleo: check $FILE
// exit: 1
// code: E204
// at: 20:3
// what: connect() of an electrical pin to a rotational flange
connector Pin
  Real v;
  flow Real i;
end Pin;
connector Flange
  Real phi;
  flow Real tau;
end Flange;
model M
  Pin p;
  Flange f;
equation
  p.v = 1;
  f.phi = 2;
  connect(p, f);
end M;
