NAME : tiny
COMMENT : four cities for the fuzzer's seed corpus
TYPE : TSP
DIMENSION : 4
EDGE_WEIGHT_TYPE : EUC_2D
NODE_COORD_SECTION
1 0 0
2 3 4
3 -3 4
4 0.5 0.25
EOF
