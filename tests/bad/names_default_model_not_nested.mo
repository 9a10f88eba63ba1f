// oleo: check $FILE
// exit: 1
// code: E206
// at: 13:8
// message: `y`
// what: without --model the file's model is checked, not the last class nested in it (here a correct helper model that hid the error)
model M
  model Helper
    Real z;
  equation
    z = 1;
  end Helper;
  Real y;
  Helper h;
end M;
