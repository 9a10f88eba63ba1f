// oleo: check $FILE
// exit: 1
// code: E208
// at: 12:5
// message: `u` is an input of the function and cannot be assigned
// what: function inputs are read-only (spec 12.2)
model AssignInput
  function clip
    input Real u;
    output Real y;
  algorithm
    u := max(u, 0);
    y := u;
  end clip;
  Real z = clip(2);
end AssignInput;
