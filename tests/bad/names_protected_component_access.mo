// oleo: check $FILE
// exit: 1
// code: E208
// at: 15:19
// message: `k` is protected in `amp` and cannot be accessed as `amp.k`
// what: a protected element is not visible through dot notation (spec 4.1)
model ReadProtected
  model Amplifier
    Real u = 1;
    Real y = k*u;
  protected
    parameter Real k = 3;
  end Amplifier;
  Amplifier amp;
  Real gain = amp.k;
end ReadProtected;
