// oleo: check $FILE
// exit: 1
// code: E208
// at: 12:13
// message: the operator record `Num` cannot be extended
// what: an operator record may only be specialised by a short class definition (spec 14.2)
model ExtendOperatorRecord
  operator record Num
    Real re;
  end Num;
  operator record Num2
    extends Num;
    Real im;
  end Num2;
  Num2 z(re = 1, im = 2);
end ExtendOperatorRecord;
