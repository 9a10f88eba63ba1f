// oleo: check $FILE
// exit: 1
// code: E208
// at: 14:3
// message: the class `Detail` is protected in `ProtectedClassUse.Lib`
// what: a protected class cannot be named from outside its class (spec 4.1)
model ProtectedClassUse
  package Lib
  protected
    model Detail
      Real x = 1;
    end Detail;
  end Lib;
  Lib.Detail d;
end ProtectedClassUse;
