*KEYWORD
*PART
lid
2,1,1
*NODE %
         1             0.0             0.0             0.0
*NODE
2,1,0,0
3,1,1,0
*ELEMENT_SHELL_THICKNESS
1,2,1,2,3,3
0.1,0.1,0.1,0.1
*END
