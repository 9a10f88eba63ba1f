// oleo: check $FILE
// exit: 1
// code: E208
// at: 17:28
// message: `Law` is final and cannot be redeclared
// what: a final element cannot be redeclared (spec 7.3.3)
model RedeclareFinal
  model Holder
    final replaceable model Law
      Real y = 1;
    end Law;
    Law l;
  end Holder;
  model Other
    Real y = 2;
  end Other;
  Holder h(redeclare model Law = Other);
end RedeclareFinal;
