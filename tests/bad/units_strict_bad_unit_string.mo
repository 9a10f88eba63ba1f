// oleo: linearize --units=strict $FILE -o $OUT/lin.json
// exit: 1
// code: E402
// at: 8:17
// message: unit = "m/s/s" of `a` is not a Modelica unit expression: only one factor may follow `/`
// what: with --units=strict a malformed unit string is an error (E402) at the string
model BadUnitStringStrict
  Real a(unit = "m/s/s");
  Real v(unit = "m/s", start = 0, fixed = true);
equation
  a = -v;
  der(v) = a;
end BadUnitStringStrict;
