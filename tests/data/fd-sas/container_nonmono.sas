begin_version
3
end_version
begin_metric
0
end_metric
27
begin_variable
var0
-1
2
Atom oc(in, sfl, b1)
NegatedAtom oc(in, sfl, b1)
end_variable
begin_variable
var1
-1
2
Atom oc(in, sfl, b2)
NegatedAtom oc(in, sfl, b2)
end_variable
begin_variable
var2
-1
2
Atom oc(in, sfr, b1)
NegatedAtom oc(in, sfr, b1)
end_variable
begin_variable
var3
-1
2
Atom oc(in, sfr, b2)
NegatedAtom oc(in, sfr, b2)
end_variable
begin_variable
var4
-1
2
Atom oc(in, sbl, b2)
NegatedAtom oc(in, sbl, b2)
end_variable
begin_variable
var5
-1
2
Atom oc(in, sbr, b1)
NegatedAtom oc(in, sbr, b1)
end_variable
begin_variable
var6
-1
2
Atom oc(in, sfm, b1)
NegatedAtom oc(in, sfm, b1)
end_variable
begin_variable
var7
-1
2
Atom oc(in, sbr, b2)
NegatedAtom oc(in, sbr, b2)
end_variable
begin_variable
var8
-1
2
Atom oc(in, sbm, b2)
NegatedAtom oc(in, sbm, b2)
end_variable
begin_variable
var9
-1
2
Atom oc(in, sbm, b1)
NegatedAtom oc(in, sbm, b1)
end_variable
begin_variable
var10
-1
2
Atom oc(in, sfl, air)
NegatedAtom oc(in, sfl, air)
end_variable
begin_variable
var11
-1
2
Atom oc(in, sfr, air)
NegatedAtom oc(in, sfr, air)
end_variable
begin_variable
var12
-1
2
Atom oc(in, sfm, air)
NegatedAtom oc(in, sfm, air)
end_variable
begin_variable
var13
-1
2
Atom oc(in, sbr, air)
NegatedAtom oc(in, sbr, air)
end_variable
begin_variable
var14
-1
2
Atom oc(in, sbm, air)
NegatedAtom oc(in, sbm, air)
end_variable
begin_variable
var15
-1
2
Atom oc(in, sbl, air)
NegatedAtom oc(in, sbl, air)
end_variable
begin_variable
var16
-1
2
Atom oc(front, b1, hand)
NegatedAtom oc(front, b1, hand)
end_variable
begin_variable
var17
-1
2
Atom oc(in, hand, b1)
NegatedAtom oc(in, hand, b1)
end_variable
begin_variable
var18
-1
2
Atom oc(left, b1, hand)
NegatedAtom oc(left, b1, hand)
end_variable
begin_variable
var19
-1
2
Atom oc(right, b1, hand)
NegatedAtom oc(right, b1, hand)
end_variable
begin_variable
var20
-1
2
Atom oc(front, b2, hand)
NegatedAtom oc(front, b2, hand)
end_variable
begin_variable
var21
-1
2
Atom oc(in, hand, b2)
NegatedAtom oc(in, hand, b2)
end_variable
begin_variable
var22
-1
2
Atom oc(left, b2, hand)
NegatedAtom oc(left, b2, hand)
end_variable
begin_variable
var23
-1
2
Atom oc(right, b2, hand)
NegatedAtom oc(right, b2, hand)
end_variable
begin_variable
var24
-1
2
Atom oc(in, sbl, b1)
NegatedAtom oc(in, sbl, b1)
end_variable
begin_variable
var25
-1
2
Atom oc(in, sfm, b2)
NegatedAtom oc(in, sfm, b2)
end_variable
begin_variable
var26
-1
2
Atom oc(in, hand, air)
NegatedAtom oc(in, hand, air)
end_variable
0
begin_state
1
1
1
1
1
1
1
1
1
0
0
0
1
0
1
0
1
1
1
1
1
1
1
1
1
0
0
end_state
begin_goal
3
24 0
25 0
26 0
end_goal
144
begin_operator
pick-space b1 sbl front left right sfl ebl sbm front back on under
2
14 0
10 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 15 -1 0
0 24 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbl front left right sfl ebl sbm front back under on
2
14 0
10 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 15 -1 0
0 24 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbl front left right sfl ebl sbm front on back under
2
14 0
10 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 15 -1 0
0 24 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbl front left right sfl ebl sbm front on under back
2
14 0
10 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 15 -1 0
0 24 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbl front left right sfl ebl sbm front under back on
2
14 0
10 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 15 -1 0
0 24 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbl front left right sfl ebl sbm front under on back
2
14 0
10 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 15 -1 0
0 24 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbm front left right sfm sbl sbr front back on under
3
15 0
13 0
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 14 -1 0
0 9 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbm front left right sfm sbl sbr front back under on
3
15 0
13 0
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 14 -1 0
0 9 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbm front left right sfm sbl sbr front on back under
3
15 0
13 0
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 14 -1 0
0 9 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbm front left right sfm sbl sbr front on under back
3
15 0
13 0
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 14 -1 0
0 9 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbm front left right sfm sbl sbr front under back on
3
15 0
13 0
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 14 -1 0
0 9 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbm front left right sfm sbl sbr front under on back
3
15 0
13 0
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 14 -1 0
0 9 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbr front left right sfr sbm ebr front back on under
2
14 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 13 -1 0
0 5 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbr front left right sfr sbm ebr front back under on
2
14 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 13 -1 0
0 5 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbr front left right sfr sbm ebr front on back under
2
14 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 13 -1 0
0 5 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbr front left right sfr sbm ebr front on under back
2
14 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 13 -1 0
0 5 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbr front left right sfr sbm ebr front under back on
2
14 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 13 -1 0
0 5 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sbr front left right sfr sbm ebr front under on back
2
14 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 13 -1 0
0 5 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfl front left right xl efl sfm front back on under
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 10 -1 0
0 0 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfl front left right xl efl sfm front back under on
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 10 -1 0
0 0 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfl front left right xl efl sfm front on back under
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 10 -1 0
0 0 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfl front left right xl efl sfm front on under back
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 10 -1 0
0 0 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfl front left right xl efl sfm front under back on
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 10 -1 0
0 0 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfl front left right xl efl sfm front under on back
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 10 -1 0
0 0 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfm front left right xm sfl sfr front back on under
2
10 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 12 -1 0
0 6 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfm front left right xm sfl sfr front back under on
2
10 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 12 -1 0
0 6 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfm front left right xm sfl sfr front on back under
2
10 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 12 -1 0
0 6 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfm front left right xm sfl sfr front on under back
2
10 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 12 -1 0
0 6 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfm front left right xm sfl sfr front under back on
2
10 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 12 -1 0
0 6 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfm front left right xm sfl sfr front under on back
2
10 0
11 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 12 -1 0
0 6 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfr front left right xr sfm efr front back on under
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 11 -1 0
0 2 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfr front left right xr sfm efr front back under on
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 11 -1 0
0 2 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfr front left right xr sfm efr front on back under
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 11 -1 0
0 2 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfr front left right xr sfm efr front on under back
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 11 -1 0
0 2 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfr front left right xr sfm efr front under back on
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 11 -1 0
0 2 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b1 sfr front left right xr sfm efr front under on back
1
12 0
7
0 16 -1 0
0 26 0 1
0 17 -1 0
0 11 -1 0
0 2 0 1
0 18 -1 0
0 19 -1 0
1
end_operator
begin_operator
pick-space b2 sbl front left right sfl ebl sbm front back on under
2
14 0
10 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 15 -1 0
0 4 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbl front left right sfl ebl sbm front back under on
2
14 0
10 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 15 -1 0
0 4 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbl front left right sfl ebl sbm front on back under
2
14 0
10 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 15 -1 0
0 4 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbl front left right sfl ebl sbm front on under back
2
14 0
10 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 15 -1 0
0 4 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbl front left right sfl ebl sbm front under back on
2
14 0
10 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 15 -1 0
0 4 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbl front left right sfl ebl sbm front under on back
2
14 0
10 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 15 -1 0
0 4 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbm front left right sfm sbl sbr front back on under
3
15 0
13 0
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 14 -1 0
0 8 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbm front left right sfm sbl sbr front back under on
3
15 0
13 0
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 14 -1 0
0 8 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbm front left right sfm sbl sbr front on back under
3
15 0
13 0
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 14 -1 0
0 8 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbm front left right sfm sbl sbr front on under back
3
15 0
13 0
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 14 -1 0
0 8 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbm front left right sfm sbl sbr front under back on
3
15 0
13 0
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 14 -1 0
0 8 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbm front left right sfm sbl sbr front under on back
3
15 0
13 0
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 14 -1 0
0 8 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbr front left right sfr sbm ebr front back on under
2
14 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 13 -1 0
0 7 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbr front left right sfr sbm ebr front back under on
2
14 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 13 -1 0
0 7 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbr front left right sfr sbm ebr front on back under
2
14 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 13 -1 0
0 7 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbr front left right sfr sbm ebr front on under back
2
14 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 13 -1 0
0 7 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbr front left right sfr sbm ebr front under back on
2
14 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 13 -1 0
0 7 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sbr front left right sfr sbm ebr front under on back
2
14 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 13 -1 0
0 7 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfl front left right xl efl sfm front back on under
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 10 -1 0
0 1 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfl front left right xl efl sfm front back under on
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 10 -1 0
0 1 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfl front left right xl efl sfm front on back under
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 10 -1 0
0 1 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfl front left right xl efl sfm front on under back
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 10 -1 0
0 1 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfl front left right xl efl sfm front under back on
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 10 -1 0
0 1 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfl front left right xl efl sfm front under on back
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 10 -1 0
0 1 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfm front left right xm sfl sfr front back on under
2
10 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 12 -1 0
0 25 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfm front left right xm sfl sfr front back under on
2
10 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 12 -1 0
0 25 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfm front left right xm sfl sfr front on back under
2
10 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 12 -1 0
0 25 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfm front left right xm sfl sfr front on under back
2
10 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 12 -1 0
0 25 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfm front left right xm sfl sfr front under back on
2
10 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 12 -1 0
0 25 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfm front left right xm sfl sfr front under on back
2
10 0
11 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 12 -1 0
0 25 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfr front left right xr sfm efr front back on under
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 11 -1 0
0 3 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfr front left right xr sfm efr front back under on
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 11 -1 0
0 3 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfr front left right xr sfm efr front on back under
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 11 -1 0
0 3 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfr front left right xr sfm efr front on under back
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 11 -1 0
0 3 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfr front left right xr sfm efr front under back on
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 11 -1 0
0 3 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
pick-space b2 sfr front left right xr sfm efr front under on back
1
12 0
7
0 20 -1 0
0 26 0 1
0 21 -1 0
0 11 -1 0
0 3 0 1
0 22 -1 0
0 23 -1 0
1
end_operator
begin_operator
place-space b1 sbl front left right sfl ebl sbm front back on under
2
14 0
10 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 15 0 1
0 24 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbl front left right sfl ebl sbm front back under on
2
14 0
10 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 15 0 1
0 24 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbl front left right sfl ebl sbm front on back under
2
14 0
10 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 15 0 1
0 24 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbl front left right sfl ebl sbm front on under back
2
14 0
10 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 15 0 1
0 24 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbl front left right sfl ebl sbm front under back on
2
14 0
10 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 15 0 1
0 24 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbl front left right sfl ebl sbm front under on back
2
14 0
10 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 15 0 1
0 24 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbm front left right sfm sbl sbr front back on under
3
15 0
13 0
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 14 0 1
0 9 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbm front left right sfm sbl sbr front back under on
3
15 0
13 0
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 14 0 1
0 9 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbm front left right sfm sbl sbr front on back under
3
15 0
13 0
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 14 0 1
0 9 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbm front left right sfm sbl sbr front on under back
3
15 0
13 0
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 14 0 1
0 9 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbm front left right sfm sbl sbr front under back on
3
15 0
13 0
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 14 0 1
0 9 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbm front left right sfm sbl sbr front under on back
3
15 0
13 0
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 14 0 1
0 9 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbr front left right sfr sbm ebr front back on under
2
14 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 13 0 1
0 5 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbr front left right sfr sbm ebr front back under on
2
14 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 13 0 1
0 5 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbr front left right sfr sbm ebr front on back under
2
14 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 13 0 1
0 5 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbr front left right sfr sbm ebr front on under back
2
14 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 13 0 1
0 5 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbr front left right sfr sbm ebr front under back on
2
14 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 13 0 1
0 5 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sbr front left right sfr sbm ebr front under on back
2
14 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 13 0 1
0 5 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfl front left right xl efl sfm front back on under
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 10 0 1
0 0 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfl front left right xl efl sfm front back under on
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 10 0 1
0 0 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfl front left right xl efl sfm front on back under
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 10 0 1
0 0 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfl front left right xl efl sfm front on under back
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 10 0 1
0 0 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfl front left right xl efl sfm front under back on
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 10 0 1
0 0 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfl front left right xl efl sfm front under on back
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 10 0 1
0 0 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfm front left right xm sfl sfr front back on under
2
10 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 12 0 1
0 6 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfm front left right xm sfl sfr front back under on
2
10 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 12 0 1
0 6 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfm front left right xm sfl sfr front on back under
2
10 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 12 0 1
0 6 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfm front left right xm sfl sfr front on under back
2
10 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 12 0 1
0 6 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfm front left right xm sfl sfr front under back on
2
10 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 12 0 1
0 6 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfm front left right xm sfl sfr front under on back
2
10 0
11 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 12 0 1
0 6 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfr front left right xr sfm efr front back on under
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 11 0 1
0 2 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfr front left right xr sfm efr front back under on
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 11 0 1
0 2 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfr front left right xr sfm efr front on back under
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 11 0 1
0 2 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfr front left right xr sfm efr front on under back
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 11 0 1
0 2 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfr front left right xr sfm efr front under back on
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 11 0 1
0 2 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b1 sfr front left right xr sfm efr front under on back
1
12 0
7
0 16 0 1
0 26 -1 0
0 17 0 1
0 11 0 1
0 2 -1 0
0 18 0 1
0 19 0 1
1
end_operator
begin_operator
place-space b2 sbl front left right sfl ebl sbm front back on under
2
14 0
10 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 15 0 1
0 4 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbl front left right sfl ebl sbm front back under on
2
14 0
10 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 15 0 1
0 4 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbl front left right sfl ebl sbm front on back under
2
14 0
10 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 15 0 1
0 4 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbl front left right sfl ebl sbm front on under back
2
14 0
10 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 15 0 1
0 4 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbl front left right sfl ebl sbm front under back on
2
14 0
10 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 15 0 1
0 4 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbl front left right sfl ebl sbm front under on back
2
14 0
10 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 15 0 1
0 4 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbm front left right sfm sbl sbr front back on under
3
15 0
13 0
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 14 0 1
0 8 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbm front left right sfm sbl sbr front back under on
3
15 0
13 0
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 14 0 1
0 8 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbm front left right sfm sbl sbr front on back under
3
15 0
13 0
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 14 0 1
0 8 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbm front left right sfm sbl sbr front on under back
3
15 0
13 0
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 14 0 1
0 8 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbm front left right sfm sbl sbr front under back on
3
15 0
13 0
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 14 0 1
0 8 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbm front left right sfm sbl sbr front under on back
3
15 0
13 0
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 14 0 1
0 8 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbr front left right sfr sbm ebr front back on under
2
14 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 13 0 1
0 7 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbr front left right sfr sbm ebr front back under on
2
14 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 13 0 1
0 7 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbr front left right sfr sbm ebr front on back under
2
14 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 13 0 1
0 7 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbr front left right sfr sbm ebr front on under back
2
14 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 13 0 1
0 7 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbr front left right sfr sbm ebr front under back on
2
14 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 13 0 1
0 7 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sbr front left right sfr sbm ebr front under on back
2
14 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 13 0 1
0 7 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfl front left right xl efl sfm front back on under
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 10 0 1
0 1 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfl front left right xl efl sfm front back under on
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 10 0 1
0 1 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfl front left right xl efl sfm front on back under
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 10 0 1
0 1 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfl front left right xl efl sfm front on under back
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 10 0 1
0 1 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfl front left right xl efl sfm front under back on
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 10 0 1
0 1 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfl front left right xl efl sfm front under on back
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 10 0 1
0 1 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfm front left right xm sfl sfr front back on under
2
10 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 12 0 1
0 25 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfm front left right xm sfl sfr front back under on
2
10 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 12 0 1
0 25 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfm front left right xm sfl sfr front on back under
2
10 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 12 0 1
0 25 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfm front left right xm sfl sfr front on under back
2
10 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 12 0 1
0 25 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfm front left right xm sfl sfr front under back on
2
10 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 12 0 1
0 25 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfm front left right xm sfl sfr front under on back
2
10 0
11 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 12 0 1
0 25 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfr front left right xr sfm efr front back on under
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 11 0 1
0 3 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfr front left right xr sfm efr front back under on
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 11 0 1
0 3 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfr front left right xr sfm efr front on back under
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 11 0 1
0 3 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfr front left right xr sfm efr front on under back
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 11 0 1
0 3 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfr front left right xr sfm efr front under back on
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 11 0 1
0 3 -1 0
0 22 0 1
0 23 0 1
1
end_operator
begin_operator
place-space b2 sfr front left right xr sfm efr front under on back
1
12 0
7
0 20 0 1
0 26 -1 0
0 21 0 1
0 11 0 1
0 3 -1 0
0 22 0 1
0 23 0 1
1
end_operator
0
