# off-screen figures (rendering issue) and the HTML report
