// Huffman labeling lives here (consistency search of design note 4.3).
