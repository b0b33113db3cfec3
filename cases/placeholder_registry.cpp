// (replaced by the case registry)
