begin_version
3
end_version
begin_metric
0
end_metric
23
begin_variable
var0
-1
2
Atom at-robby(rooma)
Atom at-robby(roomb)
end_variable
begin_variable
var1
-1
21
Atom carry(ball1, left)
Atom carry(ball10, left)
Atom carry(ball11, left)
Atom carry(ball12, left)
Atom carry(ball13, left)
Atom carry(ball14, left)
Atom carry(ball15, left)
Atom carry(ball16, left)
Atom carry(ball17, left)
Atom carry(ball18, left)
Atom carry(ball19, left)
Atom carry(ball2, left)
Atom carry(ball20, left)
Atom carry(ball3, left)
Atom carry(ball4, left)
Atom carry(ball5, left)
Atom carry(ball6, left)
Atom carry(ball7, left)
Atom carry(ball8, left)
Atom carry(ball9, left)
Atom free(left)
end_variable
begin_variable
var2
-1
21
Atom carry(ball1, right)
Atom carry(ball10, right)
Atom carry(ball11, right)
Atom carry(ball12, right)
Atom carry(ball13, right)
Atom carry(ball14, right)
Atom carry(ball15, right)
Atom carry(ball16, right)
Atom carry(ball17, right)
Atom carry(ball18, right)
Atom carry(ball19, right)
Atom carry(ball2, right)
Atom carry(ball20, right)
Atom carry(ball3, right)
Atom carry(ball4, right)
Atom carry(ball5, right)
Atom carry(ball6, right)
Atom carry(ball7, right)
Atom carry(ball8, right)
Atom carry(ball9, right)
Atom free(right)
end_variable
begin_variable
var3
-1
3
Atom at(ball1, rooma)
Atom at(ball1, roomb)
<none of those>
end_variable
begin_variable
var4
-1
3
Atom at(ball10, rooma)
Atom at(ball10, roomb)
<none of those>
end_variable
begin_variable
var5
-1
3
Atom at(ball11, rooma)
Atom at(ball11, roomb)
<none of those>
end_variable
begin_variable
var6
-1
3
Atom at(ball12, rooma)
Atom at(ball12, roomb)
<none of those>
end_variable
begin_variable
var7
-1
3
Atom at(ball13, rooma)
Atom at(ball13, roomb)
<none of those>
end_variable
begin_variable
var8
-1
3
Atom at(ball14, rooma)
Atom at(ball14, roomb)
<none of those>
end_variable
begin_variable
var9
-1
3
Atom at(ball15, rooma)
Atom at(ball15, roomb)
<none of those>
end_variable
begin_variable
var10
-1
3
Atom at(ball16, rooma)
Atom at(ball16, roomb)
<none of those>
end_variable
begin_variable
var11
-1
3
Atom at(ball17, rooma)
Atom at(ball17, roomb)
<none of those>
end_variable
begin_variable
var12
-1
3
Atom at(ball18, rooma)
Atom at(ball18, roomb)
<none of those>
end_variable
begin_variable
var13
-1
3
Atom at(ball19, rooma)
Atom at(ball19, roomb)
<none of those>
end_variable
begin_variable
var14
-1
3
Atom at(ball2, rooma)
Atom at(ball2, roomb)
<none of those>
end_variable
begin_variable
var15
-1
3
Atom at(ball20, rooma)
Atom at(ball20, roomb)
<none of those>
end_variable
begin_variable
var16
-1
3
Atom at(ball3, rooma)
Atom at(ball3, roomb)
<none of those>
end_variable
begin_variable
var17
-1
3
Atom at(ball4, rooma)
Atom at(ball4, roomb)
<none of those>
end_variable
begin_variable
var18
-1
3
Atom at(ball5, rooma)
Atom at(ball5, roomb)
<none of those>
end_variable
begin_variable
var19
-1
3
Atom at(ball6, rooma)
Atom at(ball6, roomb)
<none of those>
end_variable
begin_variable
var20
-1
3
Atom at(ball7, rooma)
Atom at(ball7, roomb)
<none of those>
end_variable
begin_variable
var21
-1
3
Atom at(ball8, rooma)
Atom at(ball8, roomb)
<none of those>
end_variable
begin_variable
var22
-1
3
Atom at(ball9, rooma)
Atom at(ball9, roomb)
<none of those>
end_variable
20
begin_mutex_group
4
3 0
3 1
1 0
2 0
end_mutex_group
begin_mutex_group
4
4 0
4 1
1 1
2 1
end_mutex_group
begin_mutex_group
4
5 0
5 1
1 2
2 2
end_mutex_group
begin_mutex_group
4
6 0
6 1
1 3
2 3
end_mutex_group
begin_mutex_group
4
7 0
7 1
1 4
2 4
end_mutex_group
begin_mutex_group
4
8 0
8 1
1 5
2 5
end_mutex_group
begin_mutex_group
4
9 0
9 1
1 6
2 6
end_mutex_group
begin_mutex_group
4
10 0
10 1
1 7
2 7
end_mutex_group
begin_mutex_group
4
11 0
11 1
1 8
2 8
end_mutex_group
begin_mutex_group
4
12 0
12 1
1 9
2 9
end_mutex_group
begin_mutex_group
4
13 0
13 1
1 10
2 10
end_mutex_group
begin_mutex_group
4
14 0
14 1
1 11
2 11
end_mutex_group
begin_mutex_group
4
15 0
15 1
1 12
2 12
end_mutex_group
begin_mutex_group
4
16 0
16 1
1 13
2 13
end_mutex_group
begin_mutex_group
4
17 0
17 1
1 14
2 14
end_mutex_group
begin_mutex_group
4
18 0
18 1
1 15
2 15
end_mutex_group
begin_mutex_group
4
19 0
19 1
1 16
2 16
end_mutex_group
begin_mutex_group
4
20 0
20 1
1 17
2 17
end_mutex_group
begin_mutex_group
4
21 0
21 1
1 18
2 18
end_mutex_group
begin_mutex_group
4
22 0
22 1
1 19
2 19
end_mutex_group
begin_state
0
20
20
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
0
end_state
begin_goal
20
3 1
4 1
5 1
6 1
7 1
8 1
9 1
10 1
11 1
12 1
13 1
14 1
15 1
16 1
17 1
18 1
19 1
20 1
21 1
22 1
end_goal
162
begin_operator
drop ball1 rooma left
1
0 0
2
0 3 -1 0
0 1 0 20
1
end_operator
begin_operator
drop ball1 rooma right
1
0 0
2
0 3 -1 0
0 2 0 20
1
end_operator
begin_operator
drop ball1 roomb left
1
0 1
2
0 3 -1 1
0 1 0 20
1
end_operator
begin_operator
drop ball1 roomb right
1
0 1
2
0 3 -1 1
0 2 0 20
1
end_operator
begin_operator
drop ball10 rooma left
1
0 0
2
0 4 -1 0
0 1 1 20
1
end_operator
begin_operator
drop ball10 rooma right
1
0 0
2
0 4 -1 0
0 2 1 20
1
end_operator
begin_operator
drop ball10 roomb left
1
0 1
2
0 4 -1 1
0 1 1 20
1
end_operator
begin_operator
drop ball10 roomb right
1
0 1
2
0 4 -1 1
0 2 1 20
1
end_operator
begin_operator
drop ball11 rooma left
1
0 0
2
0 5 -1 0
0 1 2 20
1
end_operator
begin_operator
drop ball11 rooma right
1
0 0
2
0 5 -1 0
0 2 2 20
1
end_operator
begin_operator
drop ball11 roomb left
1
0 1
2
0 5 -1 1
0 1 2 20
1
end_operator
begin_operator
drop ball11 roomb right
1
0 1
2
0 5 -1 1
0 2 2 20
1
end_operator
begin_operator
drop ball12 rooma left
1
0 0
2
0 6 -1 0
0 1 3 20
1
end_operator
begin_operator
drop ball12 rooma right
1
0 0
2
0 6 -1 0
0 2 3 20
1
end_operator
begin_operator
drop ball12 roomb left
1
0 1
2
0 6 -1 1
0 1 3 20
1
end_operator
begin_operator
drop ball12 roomb right
1
0 1
2
0 6 -1 1
0 2 3 20
1
end_operator
begin_operator
drop ball13 rooma left
1
0 0
2
0 7 -1 0
0 1 4 20
1
end_operator
begin_operator
drop ball13 rooma right
1
0 0
2
0 7 -1 0
0 2 4 20
1
end_operator
begin_operator
drop ball13 roomb left
1
0 1
2
0 7 -1 1
0 1 4 20
1
end_operator
begin_operator
drop ball13 roomb right
1
0 1
2
0 7 -1 1
0 2 4 20
1
end_operator
begin_operator
drop ball14 rooma left
1
0 0
2
0 8 -1 0
0 1 5 20
1
end_operator
begin_operator
drop ball14 rooma right
1
0 0
2
0 8 -1 0
0 2 5 20
1
end_operator
begin_operator
drop ball14 roomb left
1
0 1
2
0 8 -1 1
0 1 5 20
1
end_operator
begin_operator
drop ball14 roomb right
1
0 1
2
0 8 -1 1
0 2 5 20
1
end_operator
begin_operator
drop ball15 rooma left
1
0 0
2
0 9 -1 0
0 1 6 20
1
end_operator
begin_operator
drop ball15 rooma right
1
0 0
2
0 9 -1 0
0 2 6 20
1
end_operator
begin_operator
drop ball15 roomb left
1
0 1
2
0 9 -1 1
0 1 6 20
1
end_operator
begin_operator
drop ball15 roomb right
1
0 1
2
0 9 -1 1
0 2 6 20
1
end_operator
begin_operator
drop ball16 rooma left
1
0 0
2
0 10 -1 0
0 1 7 20
1
end_operator
begin_operator
drop ball16 rooma right
1
0 0
2
0 10 -1 0
0 2 7 20
1
end_operator
begin_operator
drop ball16 roomb left
1
0 1
2
0 10 -1 1
0 1 7 20
1
end_operator
begin_operator
drop ball16 roomb right
1
0 1
2
0 10 -1 1
0 2 7 20
1
end_operator
begin_operator
drop ball17 rooma left
1
0 0
2
0 11 -1 0
0 1 8 20
1
end_operator
begin_operator
drop ball17 rooma right
1
0 0
2
0 11 -1 0
0 2 8 20
1
end_operator
begin_operator
drop ball17 roomb left
1
0 1
2
0 11 -1 1
0 1 8 20
1
end_operator
begin_operator
drop ball17 roomb right
1
0 1
2
0 11 -1 1
0 2 8 20
1
end_operator
begin_operator
drop ball18 rooma left
1
0 0
2
0 12 -1 0
0 1 9 20
1
end_operator
begin_operator
drop ball18 rooma right
1
0 0
2
0 12 -1 0
0 2 9 20
1
end_operator
begin_operator
drop ball18 roomb left
1
0 1
2
0 12 -1 1
0 1 9 20
1
end_operator
begin_operator
drop ball18 roomb right
1
0 1
2
0 12 -1 1
0 2 9 20
1
end_operator
begin_operator
drop ball19 rooma left
1
0 0
2
0 13 -1 0
0 1 10 20
1
end_operator
begin_operator
drop ball19 rooma right
1
0 0
2
0 13 -1 0
0 2 10 20
1
end_operator
begin_operator
drop ball19 roomb left
1
0 1
2
0 13 -1 1
0 1 10 20
1
end_operator
begin_operator
drop ball19 roomb right
1
0 1
2
0 13 -1 1
0 2 10 20
1
end_operator
begin_operator
drop ball2 rooma left
1
0 0
2
0 14 -1 0
0 1 11 20
1
end_operator
begin_operator
drop ball2 rooma right
1
0 0
2
0 14 -1 0
0 2 11 20
1
end_operator
begin_operator
drop ball2 roomb left
1
0 1
2
0 14 -1 1
0 1 11 20
1
end_operator
begin_operator
drop ball2 roomb right
1
0 1
2
0 14 -1 1
0 2 11 20
1
end_operator
begin_operator
drop ball20 rooma left
1
0 0
2
0 15 -1 0
0 1 12 20
1
end_operator
begin_operator
drop ball20 rooma right
1
0 0
2
0 15 -1 0
0 2 12 20
1
end_operator
begin_operator
drop ball20 roomb left
1
0 1
2
0 15 -1 1
0 1 12 20
1
end_operator
begin_operator
drop ball20 roomb right
1
0 1
2
0 15 -1 1
0 2 12 20
1
end_operator
begin_operator
drop ball3 rooma left
1
0 0
2
0 16 -1 0
0 1 13 20
1
end_operator
begin_operator
drop ball3 rooma right
1
0 0
2
0 16 -1 0
0 2 13 20
1
end_operator
begin_operator
drop ball3 roomb left
1
0 1
2
0 16 -1 1
0 1 13 20
1
end_operator
begin_operator
drop ball3 roomb right
1
0 1
2
0 16 -1 1
0 2 13 20
1
end_operator
begin_operator
drop ball4 rooma left
1
0 0
2
0 17 -1 0
0 1 14 20
1
end_operator
begin_operator
drop ball4 rooma right
1
0 0
2
0 17 -1 0
0 2 14 20
1
end_operator
begin_operator
drop ball4 roomb left
1
0 1
2
0 17 -1 1
0 1 14 20
1
end_operator
begin_operator
drop ball4 roomb right
1
0 1
2
0 17 -1 1
0 2 14 20
1
end_operator
begin_operator
drop ball5 rooma left
1
0 0
2
0 18 -1 0
0 1 15 20
1
end_operator
begin_operator
drop ball5 rooma right
1
0 0
2
0 18 -1 0
0 2 15 20
1
end_operator
begin_operator
drop ball5 roomb left
1
0 1
2
0 18 -1 1
0 1 15 20
1
end_operator
begin_operator
drop ball5 roomb right
1
0 1
2
0 18 -1 1
0 2 15 20
1
end_operator
begin_operator
drop ball6 rooma left
1
0 0
2
0 19 -1 0
0 1 16 20
1
end_operator
begin_operator
drop ball6 rooma right
1
0 0
2
0 19 -1 0
0 2 16 20
1
end_operator
begin_operator
drop ball6 roomb left
1
0 1
2
0 19 -1 1
0 1 16 20
1
end_operator
begin_operator
drop ball6 roomb right
1
0 1
2
0 19 -1 1
0 2 16 20
1
end_operator
begin_operator
drop ball7 rooma left
1
0 0
2
0 20 -1 0
0 1 17 20
1
end_operator
begin_operator
drop ball7 rooma right
1
0 0
2
0 20 -1 0
0 2 17 20
1
end_operator
begin_operator
drop ball7 roomb left
1
0 1
2
0 20 -1 1
0 1 17 20
1
end_operator
begin_operator
drop ball7 roomb right
1
0 1
2
0 20 -1 1
0 2 17 20
1
end_operator
begin_operator
drop ball8 rooma left
1
0 0
2
0 21 -1 0
0 1 18 20
1
end_operator
begin_operator
drop ball8 rooma right
1
0 0
2
0 21 -1 0
0 2 18 20
1
end_operator
begin_operator
drop ball8 roomb left
1
0 1
2
0 21 -1 1
0 1 18 20
1
end_operator
begin_operator
drop ball8 roomb right
1
0 1
2
0 21 -1 1
0 2 18 20
1
end_operator
begin_operator
drop ball9 rooma left
1
0 0
2
0 22 -1 0
0 1 19 20
1
end_operator
begin_operator
drop ball9 rooma right
1
0 0
2
0 22 -1 0
0 2 19 20
1
end_operator
begin_operator
drop ball9 roomb left
1
0 1
2
0 22 -1 1
0 1 19 20
1
end_operator
begin_operator
drop ball9 roomb right
1
0 1
2
0 22 -1 1
0 2 19 20
1
end_operator
begin_operator
move rooma roomb
0
1
0 0 0 1
1
end_operator
begin_operator
move roomb rooma
0
1
0 0 1 0
1
end_operator
begin_operator
pick ball1 rooma left
1
0 0
2
0 3 0 2
0 1 20 0
1
end_operator
begin_operator
pick ball1 rooma right
1
0 0
2
0 3 0 2
0 2 20 0
1
end_operator
begin_operator
pick ball1 roomb left
1
0 1
2
0 3 1 2
0 1 20 0
1
end_operator
begin_operator
pick ball1 roomb right
1
0 1
2
0 3 1 2
0 2 20 0
1
end_operator
begin_operator
pick ball10 rooma left
1
0 0
2
0 4 0 2
0 1 20 1
1
end_operator
begin_operator
pick ball10 rooma right
1
0 0
2
0 4 0 2
0 2 20 1
1
end_operator
begin_operator
pick ball10 roomb left
1
0 1
2
0 4 1 2
0 1 20 1
1
end_operator
begin_operator
pick ball10 roomb right
1
0 1
2
0 4 1 2
0 2 20 1
1
end_operator
begin_operator
pick ball11 rooma left
1
0 0
2
0 5 0 2
0 1 20 2
1
end_operator
begin_operator
pick ball11 rooma right
1
0 0
2
0 5 0 2
0 2 20 2
1
end_operator
begin_operator
pick ball11 roomb left
1
0 1
2
0 5 1 2
0 1 20 2
1
end_operator
begin_operator
pick ball11 roomb right
1
0 1
2
0 5 1 2
0 2 20 2
1
end_operator
begin_operator
pick ball12 rooma left
1
0 0
2
0 6 0 2
0 1 20 3
1
end_operator
begin_operator
pick ball12 rooma right
1
0 0
2
0 6 0 2
0 2 20 3
1
end_operator
begin_operator
pick ball12 roomb left
1
0 1
2
0 6 1 2
0 1 20 3
1
end_operator
begin_operator
pick ball12 roomb right
1
0 1
2
0 6 1 2
0 2 20 3
1
end_operator
begin_operator
pick ball13 rooma left
1
0 0
2
0 7 0 2
0 1 20 4
1
end_operator
begin_operator
pick ball13 rooma right
1
0 0
2
0 7 0 2
0 2 20 4
1
end_operator
begin_operator
pick ball13 roomb left
1
0 1
2
0 7 1 2
0 1 20 4
1
end_operator
begin_operator
pick ball13 roomb right
1
0 1
2
0 7 1 2
0 2 20 4
1
end_operator
begin_operator
pick ball14 rooma left
1
0 0
2
0 8 0 2
0 1 20 5
1
end_operator
begin_operator
pick ball14 rooma right
1
0 0
2
0 8 0 2
0 2 20 5
1
end_operator
begin_operator
pick ball14 roomb left
1
0 1
2
0 8 1 2
0 1 20 5
1
end_operator
begin_operator
pick ball14 roomb right
1
0 1
2
0 8 1 2
0 2 20 5
1
end_operator
begin_operator
pick ball15 rooma left
1
0 0
2
0 9 0 2
0 1 20 6
1
end_operator
begin_operator
pick ball15 rooma right
1
0 0
2
0 9 0 2
0 2 20 6
1
end_operator
begin_operator
pick ball15 roomb left
1
0 1
2
0 9 1 2
0 1 20 6
1
end_operator
begin_operator
pick ball15 roomb right
1
0 1
2
0 9 1 2
0 2 20 6
1
end_operator
begin_operator
pick ball16 rooma left
1
0 0
2
0 10 0 2
0 1 20 7
1
end_operator
begin_operator
pick ball16 rooma right
1
0 0
2
0 10 0 2
0 2 20 7
1
end_operator
begin_operator
pick ball16 roomb left
1
0 1
2
0 10 1 2
0 1 20 7
1
end_operator
begin_operator
pick ball16 roomb right
1
0 1
2
0 10 1 2
0 2 20 7
1
end_operator
begin_operator
pick ball17 rooma left
1
0 0
2
0 11 0 2
0 1 20 8
1
end_operator
begin_operator
pick ball17 rooma right
1
0 0
2
0 11 0 2
0 2 20 8
1
end_operator
begin_operator
pick ball17 roomb left
1
0 1
2
0 11 1 2
0 1 20 8
1
end_operator
begin_operator
pick ball17 roomb right
1
0 1
2
0 11 1 2
0 2 20 8
1
end_operator
begin_operator
pick ball18 rooma left
1
0 0
2
0 12 0 2
0 1 20 9
1
end_operator
begin_operator
pick ball18 rooma right
1
0 0
2
0 12 0 2
0 2 20 9
1
end_operator
begin_operator
pick ball18 roomb left
1
0 1
2
0 12 1 2
0 1 20 9
1
end_operator
begin_operator
pick ball18 roomb right
1
0 1
2
0 12 1 2
0 2 20 9
1
end_operator
begin_operator
pick ball19 rooma left
1
0 0
2
0 13 0 2
0 1 20 10
1
end_operator
begin_operator
pick ball19 rooma right
1
0 0
2
0 13 0 2
0 2 20 10
1
end_operator
begin_operator
pick ball19 roomb left
1
0 1
2
0 13 1 2
0 1 20 10
1
end_operator
begin_operator
pick ball19 roomb right
1
0 1
2
0 13 1 2
0 2 20 10
1
end_operator
begin_operator
pick ball2 rooma left
1
0 0
2
0 14 0 2
0 1 20 11
1
end_operator
begin_operator
pick ball2 rooma right
1
0 0
2
0 14 0 2
0 2 20 11
1
end_operator
begin_operator
pick ball2 roomb left
1
0 1
2
0 14 1 2
0 1 20 11
1
end_operator
begin_operator
pick ball2 roomb right
1
0 1
2
0 14 1 2
0 2 20 11
1
end_operator
begin_operator
pick ball20 rooma left
1
0 0
2
0 15 0 2
0 1 20 12
1
end_operator
begin_operator
pick ball20 rooma right
1
0 0
2
0 15 0 2
0 2 20 12
1
end_operator
begin_operator
pick ball20 roomb left
1
0 1
2
0 15 1 2
0 1 20 12
1
end_operator
begin_operator
pick ball20 roomb right
1
0 1
2
0 15 1 2
0 2 20 12
1
end_operator
begin_operator
pick ball3 rooma left
1
0 0
2
0 16 0 2
0 1 20 13
1
end_operator
begin_operator
pick ball3 rooma right
1
0 0
2
0 16 0 2
0 2 20 13
1
end_operator
begin_operator
pick ball3 roomb left
1
0 1
2
0 16 1 2
0 1 20 13
1
end_operator
begin_operator
pick ball3 roomb right
1
0 1
2
0 16 1 2
0 2 20 13
1
end_operator
begin_operator
pick ball4 rooma left
1
0 0
2
0 17 0 2
0 1 20 14
1
end_operator
begin_operator
pick ball4 rooma right
1
0 0
2
0 17 0 2
0 2 20 14
1
end_operator
begin_operator
pick ball4 roomb left
1
0 1
2
0 17 1 2
0 1 20 14
1
end_operator
begin_operator
pick ball4 roomb right
1
0 1
2
0 17 1 2
0 2 20 14
1
end_operator
begin_operator
pick ball5 rooma left
1
0 0
2
0 18 0 2
0 1 20 15
1
end_operator
begin_operator
pick ball5 rooma right
1
0 0
2
0 18 0 2
0 2 20 15
1
end_operator
begin_operator
pick ball5 roomb left
1
0 1
2
0 18 1 2
0 1 20 15
1
end_operator
begin_operator
pick ball5 roomb right
1
0 1
2
0 18 1 2
0 2 20 15
1
end_operator
begin_operator
pick ball6 rooma left
1
0 0
2
0 19 0 2
0 1 20 16
1
end_operator
begin_operator
pick ball6 rooma right
1
0 0
2
0 19 0 2
0 2 20 16
1
end_operator
begin_operator
pick ball6 roomb left
1
0 1
2
0 19 1 2
0 1 20 16
1
end_operator
begin_operator
pick ball6 roomb right
1
0 1
2
0 19 1 2
0 2 20 16
1
end_operator
begin_operator
pick ball7 rooma left
1
0 0
2
0 20 0 2
0 1 20 17
1
end_operator
begin_operator
pick ball7 rooma right
1
0 0
2
0 20 0 2
0 2 20 17
1
end_operator
begin_operator
pick ball7 roomb left
1
0 1
2
0 20 1 2
0 1 20 17
1
end_operator
begin_operator
pick ball7 roomb right
1
0 1
2
0 20 1 2
0 2 20 17
1
end_operator
begin_operator
pick ball8 rooma left
1
0 0
2
0 21 0 2
0 1 20 18
1
end_operator
begin_operator
pick ball8 rooma right
1
0 0
2
0 21 0 2
0 2 20 18
1
end_operator
begin_operator
pick ball8 roomb left
1
0 1
2
0 21 1 2
0 1 20 18
1
end_operator
begin_operator
pick ball8 roomb right
1
0 1
2
0 21 1 2
0 2 20 18
1
end_operator
begin_operator
pick ball9 rooma left
1
0 0
2
0 22 0 2
0 1 20 19
1
end_operator
begin_operator
pick ball9 rooma right
1
0 0
2
0 22 0 2
0 2 20 19
1
end_operator
begin_operator
pick ball9 roomb left
1
0 1
2
0 22 1 2
0 1 20 19
1
end_operator
begin_operator
pick ball9 roomb right
1
0 1
2
0 22 1 2
0 2 20 19
1
end_operator
0
