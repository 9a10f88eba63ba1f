// A record bound as a whole: by a record constructor (positional and named fields, the
// rest keep their defaults) and by another record instance.
model RecordBindings
  record Data
    Real a = 1;
    Real b = 2;
    Real c = 3;
  end Data;
  parameter Data d1 = Data(10, c = 30);
  parameter Data d2 = d1;
  Data d3 = Data(a = time, b = 2 * time);
  Real s = d2.a + d2.b + d2.c + d3.a + d3.b + d3.c;
  annotation(experiment(StopTime = 1));
end RecordBindings;
