// oleo: check $FILE
// exit: 1
// code: E208
// at: 12:3
// message: `c` is `input`, but `Signals` has elements that are already input or output
// what: input on a connector component whose elements have input/output is a conflict (spec 4.4.2.2)
model DirectionClash
  connector Signals
    Real a;
    output Real b;
  end Signals;
  input Signals c(a = 1, b = 2);
end DirectionClash;
