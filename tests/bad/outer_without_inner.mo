// oleo: check $FILE
// exit: 1
// code: E102
// at: 9:16
// message: has no matching `inner g`
// what: an `outer` element with no `inner` of that name in any enclosing model
model M
  model Part
    outer Real g;
    Real x = g;
  end Part;
  Part p;
end M;
