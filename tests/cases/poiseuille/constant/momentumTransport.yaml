model: constant
