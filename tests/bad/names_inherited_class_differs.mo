// oleo: check $FILE
// exit: 1
// code: E104
// at: 13:9
// message: `Part` is declared here and also inherited from `Base` as a different class
// what: an inherited class and a local one of the same name must be identical (spec 7.1)
model ClassClash
  model Base
    model Part
      Real x = 1;
    end Part;
  end Base;
  model Part
    Real x = 2;
  end Part;
  extends Base;
  Part p;
end ClassClash;
