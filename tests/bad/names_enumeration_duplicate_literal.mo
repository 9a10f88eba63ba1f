// oleo: check $FILE
// exit: 1
// code: E104
// at: 8:39
// message: the enumeration literal `low` is declared twice
// what: enumeration literals must be distinct (spec 4.9.5)
model TwiceLow
  type Level = enumeration(low, high, low);
  Level l = Level.high;
end TwiceLow;
