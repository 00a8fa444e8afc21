length: .nan
width: .inf
a_max: "fast"
type: 99999999999999999999
