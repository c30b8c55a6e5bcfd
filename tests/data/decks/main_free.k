*KEYWORD
*TITLE
free-format deck with an include
*INCLUDE
included_nodes.k
*PART
block
1,1,1
*SECTION_SOLID
1,1
*MAT_ELASTIC
1,7.85e-9,210000.0,0.3
*ELEMENT_SOLID
1,1,1,2,3,4,5,6,7,8
*END
