// PROFILE: ps_2_b
// STATIC: "A" "0..3" [ps20b] [PC]
// STATIC: "B" "-1..1" [XBOX]
// DYNAMIC: "C" "0..2" [= 1]
// DYNAMIC: "D" "0..1" [ps30] [= $A]
// SKIP: ($A * 2 + $C) / 3 >= 2 || !($C != 1) && $A <= 1
// SKIP: $A - $C < -1 [ps20b]
// SKIP $A
